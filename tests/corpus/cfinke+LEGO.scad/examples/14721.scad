use <../LEGO.scad>;

block(
    width=4,
    length=4,
	brand="duplo",
	stud_type="hollow",
	height=1/2
);
