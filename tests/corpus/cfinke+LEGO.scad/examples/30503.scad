use <../LEGO.scad>;

block(
    width=4,
    length=4,
    height=1/3,
    type="wing",
    wing_type="left",
    wing_end_width=1,
    stud_notches=true
);