# Plugins built only for the tests (a wrong-ABI plugin, a throwing factory, ...).
