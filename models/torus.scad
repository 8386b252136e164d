// torus: one loop (the paper's Figure 8 walk-through).
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([0, 2, 0]) cube(4, center=true);
translate([-3, 4, 0]) cube(4, center=true);
translate([3, 5, 0]) cube(4, center=true);
translate([0, 7, 0]) cube(4, center=true);
