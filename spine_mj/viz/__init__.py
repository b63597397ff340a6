"""Visualisation from recorded arrays (rerun); imported only where used, never by the core."""
