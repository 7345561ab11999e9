"""Training: replay buffer, configuration, the trainer loop and its logging."""
