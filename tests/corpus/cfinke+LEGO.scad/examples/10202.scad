use <../LEGO.scad>;

block(
    width=6,
    length=6,
    height=1/3,
    type="tile"
);