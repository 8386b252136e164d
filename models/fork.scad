// fork: a split.
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([3, 0, 0]) cube(4, center=true);
translate([0, 3, 0]) cube(4, center=true);
translate([6, 3, 0]) cube(4, center=true);
