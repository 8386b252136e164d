// crown: a 1-to-4 split at one height.
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([0, 0, 0]) cube(4, center=true);
translate([-3, 3, -3]) cube(4, center=true);
translate([3, 3, -3]) cube(4, center=true);
translate([-3, 3, 3]) cube(4, center=true);
translate([3, 3, 3]) cube(4, center=true);
