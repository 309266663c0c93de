"""PoseFinder: navigation goals on the right lane from the detected road (thesis §4.3)."""
