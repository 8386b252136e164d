use <../LEGO.scad>;

block(
    width=3,
    length=12,
    height=1/3,
    type="wing",
    wing_type="left",
    wing_base_length=1,
    wing_end_width=1,
    stud_notches=true
);