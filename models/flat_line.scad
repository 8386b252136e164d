// flat_line: all events at the same two heights.
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([-6, 0, -6]) cube(4, center=true);
translate([-3, 0, -3]) cube(4, center=true);
translate([0, 0, 0]) cube(4, center=true);
translate([3, 0, 3]) cube(4, center=true);
translate([6, 0, 6]) cube(4, center=true);
