"""The adapter kit: attention forwards, imaging, weights and the Hub, the HubAdapter base, predictions, image files,
scene layouts that calibration and evaluation share."""
