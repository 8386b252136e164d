"""OpenSCAD programs with bad arguments, and what OpenSCAD 2021.01 makes of them.

The table was measured with the OpenSCAD 2021.01 binary; scad/test_evaluate
checks our evaluator against it, crosschecks/test_openscad_evaluation the
binary itself.
"""

UNIT = [[0, 0, 0], [1, 1, 1]]

# source -> boxes OpenSCAD 2021.01 makes of it, and whether it warns
FALLBACKS = {
    "cube();": ([UNIT], False),
    "cube(2);": ([[[0, 0, 0], [2, 2, 2]]], False),
    "cube([1, 2, 3]);": ([[[0, 0, 0], [1, 2, 3]]], False),
    "cube(size=[1, 2, 3], center=true);": ([[[-0.5, -1, -1.5], [0.5, 1, 1.5]]], False),
    "cube(2, true);": ([[[-1, -1, -1], [1, 1, 1]]], False),
    "cube(center=1);": ([UNIT], False),
    'cube(center="true");': ([UNIT], False),
    "cube(size=undef);": ([UNIT], False),
    'cube([2, "a", 3]);': ([[[0, 0, 0], [2, 1, 1]]], True),
    "cube([1, 2, true]);": ([[[0, 0, 0], [1, 2, 1]]], True),
    "cube([undef, 2, 3]);": ([UNIT], True),
    "cube([2, 3]);": ([UNIT], True),
    "cube([1, 2, 3, 4]);": ([UNIT], True),
    'cube("x");': ([UNIT], True),
    "cube(true);": ([UNIT], True),
    "cube([1, [2], 3]);": ([UNIT], True),
    "cube(-[1, 2, 3]); cube(1);": ([UNIT], True),
    "cube(+[1, 2, 3]);": ([[[0, 0, 0], [1, 2, 3]]], False),
    "cube(-(-2));": ([[[0, 0, 0], [2, 2, 2]]], False),
    "cube(foo=1);": ([UNIT], True),
    "cube(1, true, 3);": ([[[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]]], True),
    "cube(size=2, 3);": ([[[0, 0, 0], [3, 3, 3]]], False),
    "cube(2, size=3);": ([[[0, 0, 0], [3, 3, 3]]], True),
    "cube(size=[1,2,3], center=true, center=false);": ([[[0, 0, 0], [1, 2, 3]]], True),
    "cube(1) cube(2);": ([UNIT], True),
    "translate([1, 2]) cube();": ([[[1, 2, 0], [2, 3, 1]]], False),
    "translate(v=[1, 2, 3]) cube();": ([[[1, 2, 3], [2, 3, 4]]], False),
    'translate(["a", 1]) cube();': ([UNIT], True),
    "translate([1, true]) cube();": ([UNIT], True),
    "translate([1, 2, 3, 4]) cube();": ([UNIT], True),
    "translate(5) cube();": ([UNIT], True),
    'translate([1, "a", 2]) cube();': ([UNIT], True),
    "translate() cube();": ([UNIT], True),
    "translate(x=1) cube();": ([UNIT], True),
    "translate([1, 2], 5) cube();": ([[[1, 2, 0], [2, 3, 1]]], True),
    "translate([1, 2, 3], v=[4, 5, 6]) cube();": ([[[4, 5, 6], [5, 6, 7]]], True),
    "union(1) cube();": ([UNIT], False),
    "translate([1, 2]) translate([0.5, 0, 1]) cube(center=true);": (
        [[[1, 1.5, 0.5], [2, 2.5, 1.5]]],
        False,
    ),
    "cube(0); cube(1);": ([UNIT], True),
    "cube([1, -1, 1]); cube(1);": ([UNIT], True),
}
