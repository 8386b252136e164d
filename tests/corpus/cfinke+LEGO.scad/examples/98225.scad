use <../LEGO.scad>;

block(
    width=2,
    length=2,
	brand="duplo",
	type="round",
	height=2,
	stud_notches=true,
	stud_type="hollow"
);
