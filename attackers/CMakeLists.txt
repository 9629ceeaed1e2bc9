# Attacker plugins.
