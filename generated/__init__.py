# GENERATED FILE - DO NOT EDIT. Written by derive/generate.py.
"""Output of derive/: the schema, SymPy-derived expressions and kernels, CasADi Functions."""
