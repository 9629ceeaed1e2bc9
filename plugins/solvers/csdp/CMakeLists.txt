# CSDP solver plugin.
