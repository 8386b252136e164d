// edge_contact: two cubes sharing only an edge: two separate pieces, with a warning.
cube(1);
translate([1, 1, 0]) cube(1);
