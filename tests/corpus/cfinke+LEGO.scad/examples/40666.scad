use <../LEGO.scad>;

block(
    width=2,
    length=4,
	brand="duplo",
	stud_type="hollow",
	height=1/2
);
