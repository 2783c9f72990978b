"""The adapter kit: attention forwards, imaging, weights and the Hub, predictions, image files."""
