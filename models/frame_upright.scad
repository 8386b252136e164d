// frame_upright: a square frame standing upright: one loop.
cube([3, 1, 1]);
translate([0, 0, 2]) cube([3, 1, 1]);
cube([1, 1, 3]);
translate([2, 0, 0]) cube([1, 1, 3]);
