"""Pictures: frames of a dataset (BEV + cameras + depth)."""
