"""Lane-marking detection: camera image -> marking pixels -> ground points -> tracked road model."""
