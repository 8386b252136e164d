// lattice: three components join into one at a single height (3 arcs below, 1 above).
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([-6, 0, 0]) cube(4, center=true);
translate([6, 0, 0]) cube(4, center=true);
translate([0, 0, 0]) cube(4, center=true);
translate([-3, 3, 0]) cube(4, center=true);
translate([3, 3, 0]) cube(4, center=true);
translate([0, 6, 0]) cube(4, center=true);
translate([-6, 6, 0]) cube(4, center=true);
translate([6, 6, 0]) cube(4, center=true);
