"""Visualisation from recorded arrays (rerun). Imported only where used; the core never imports it."""
