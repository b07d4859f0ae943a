# GENERATED FILE - DO NOT EDIT. Written by derive/generate.py.
"""Output of derive/: SymPy-derived expressions and CasADi-generated C."""
