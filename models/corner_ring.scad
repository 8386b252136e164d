// Three bars in a C, closed by a fourth that touches two of them only at
// corners: the contacts do not count, so there is no hole and no loop.
cube([3, 1, 1]);
translate([2, 1, 0]) cube([1, 2, 1]);
translate([0, 2, 0]) cube([2, 1, 1]);
translate([-1, 1, 0]) cube([1, 1, 1]);
