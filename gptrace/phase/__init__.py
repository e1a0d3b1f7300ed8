"""Phase functions: how a participating medium scatters light (isotropic, hg)."""
