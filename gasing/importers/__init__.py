"""Importers: mechanisms described elsewhere, read into :class:`gasing.Mechanism`.

Each importer reads another project's own files (a URDF with loop closures, the parroblib
database's CSV tables) and builds a mechanism from validated values only: nothing read is ever
executed.
"""
