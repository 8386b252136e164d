import sys

from reeb_scad.cli import main

sys.exit(main())
