// A ring of two stacked layers: the hole narrows from 3x3 below to 1x1 above.
cube([5, 1, 1]);
translate([0, 4, 0]) cube([5, 1, 1]);
translate([0, 1, 0]) cube([1, 3, 1]);
translate([4, 1, 0]) cube([1, 3, 1]);
translate([0, 0, 1]) cube([5, 2, 1]);
translate([0, 3, 1]) cube([5, 2, 1]);
translate([0, 2, 1]) cube([2, 1, 1]);
translate([3, 2, 1]) cube([2, 1, 1]);
