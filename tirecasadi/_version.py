"""The package version, in one place (imported by the package, the CLI, the cache key and the FMU)."""
__version__ = "0.1.0"
