// stair_ring: two bars, and two crossing bars resting on their ends: a (2,2) node, no loop.
cube([1, 3, 1]);
translate([2, 0, 0]) cube([1, 3, 1]);
translate([0, 0, 1]) cube([3, 1, 1]);
translate([0, 2, 1]) cube([3, 1, 1]);
