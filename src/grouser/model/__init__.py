"""The compiled model's schema: the Model, Workspace and Inputs arrays and the names of their
columns. A leaf: it imports nothing of grouser, so the kernels and the compiler both stand on it."""
