use <../LEGO.scad>;

block(
    width=1,
    length=1,
	type="round",
	height=1/3,
	stud_type="hollow"
);
