"""Load cases a researcher runs: pure-moment forward dynamics and quasi-static range of motion."""
