# MAS connectivity game.
