from reeb_scad.command import run

run()
