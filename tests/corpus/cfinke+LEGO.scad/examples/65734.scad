use <../LEGO.scad>;

block(
    width=1,
    length=4,
	type="curve",
	curve_type="convex",
	height=2+(2/3)
);
