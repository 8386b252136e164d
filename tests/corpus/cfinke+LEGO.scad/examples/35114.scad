use <../LEGO.scad>;

block(
    width=2,
    length=3,
	brand="duplo",
	type="slope"
);
