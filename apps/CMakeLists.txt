# The gig command-line program.
