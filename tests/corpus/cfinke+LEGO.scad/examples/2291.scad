use <../LEGO.scad>;

block(
    width=2,
    length=10,
	brand="duplo",
	stud_type="hollow"
);
