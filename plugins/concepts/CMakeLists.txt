# Concept plugins.
