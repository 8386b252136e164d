use <../LEGO.scad>;

block(
    width=4,
    length=4,
	type="round-tile",
	height=2/3,
	stud_notches=true,
	round_radius=1
);

// This doesn't match the real brick along the flat edges.
