"""Reeb graphs computed directly from the boxes, by sweeping the height."""
