# Command-line checks of the turner tool: bad input gives one clear line and a non-zero exit.
