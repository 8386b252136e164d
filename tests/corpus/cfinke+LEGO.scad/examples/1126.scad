use <../LEGO.scad>;

block(
    width=1,
    length=2,
	type="round-tile",
	height=1/3
);
