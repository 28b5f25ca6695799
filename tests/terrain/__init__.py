"""Rigid terrain: queries, building from specs and files, generators, meshes and their box tree."""
