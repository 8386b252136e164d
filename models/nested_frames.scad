// Two square frames lying flat, one inside the other: two solids, two tori.
union() {
    cube([7, 1, 1]);
    translate([0, 6, 0]) cube([7, 1, 1]);
    translate([0, 1, 0]) cube([1, 5, 1]);
    translate([6, 1, 0]) cube([1, 5, 1]);
}
union() {
    translate([2, 2, 0]) cube([3, 1, 1]);
    translate([2, 4, 0]) cube([3, 1, 1]);
    translate([2, 3, 0]) cube([1, 1, 1]);
    translate([4, 3, 0]) cube([1, 1, 1]);
}
