// vert_line: box events that change nothing.
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([0, 0, 0]) cube(4, center=true);
translate([3, 3, 0]) cube(4, center=true);
translate([0, 6, 0]) cube(4, center=true);
translate([-3, 9, 0]) cube(4, center=true);
