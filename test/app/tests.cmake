# Script-driven tests of the app (install, documented examples): see the files named below.
