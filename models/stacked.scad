// stacked: two cubes stacked face to face: one arc.
cube(1);
translate([0, 0, 1]) cube(1);
