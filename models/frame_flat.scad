// frame_flat: a square frame lying flat: one arc as a solid, a loop as a surface.
cube([3, 1, 1]);
translate([0, 2, 0]) cube([3, 1, 1]);
cube([1, 3, 1]);
translate([2, 0, 0]) cube([1, 3, 1]);
