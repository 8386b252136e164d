// kissing_torus: cubes meet only face to face (y=2, y=6): the published algorithm misses it.
// A model of the seed paper: cubes of side 4; its height axis is y (--axis y).
translate([0, 0, 0]) cube(4, center=true);
translate([-3, 4, 0]) cube(4, center=true);
translate([3, 4, 0]) cube(4, center=true);
translate([0, 8, 0]) cube(4, center=true);
