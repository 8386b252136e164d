// A cup: a floor, four walls, and a cube standing inside on the floor.
// As a surface (axis z) the floor's top is a second minimum, inside the cup.
cube([5, 5, 1]);
translate([0, 0, 1]) cube([5, 1, 3]);
translate([0, 4, 1]) cube([5, 1, 3]);
translate([0, 1, 1]) cube([1, 3, 3]);
translate([4, 1, 1]) cube([1, 3, 3]);
translate([2, 2, 1]) cube([1, 1, 1]);
