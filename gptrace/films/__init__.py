"""Films: where the samples of a render are reconstructed into pixels."""
