use <../LEGO.scad>;

block(
    width=3,
    length=8,
    height=1/3,
    type="wing",
    wing_type="right",
    wing_base_length=3,
    wing_end_width=1,
    stud_notches=true
);