"""Post-processing of stage outputs: stress-strain curves, moduli, hysteresis, onsets."""
