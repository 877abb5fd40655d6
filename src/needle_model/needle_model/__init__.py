"""Needle-tissue virtual-springs model (paper section II), Jacobians, K_T estimator,
kinematic model, model-update node."""
