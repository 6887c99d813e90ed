"""Deformation functions: pure, trajectory in -> new trajectory out, registered by name.

Templates name their deformation (`deformation = "object_distance"`); `registry` maps the
name to the function, so a new task pack needs only its data and its functions.
"""
