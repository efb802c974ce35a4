# Benchmarks: programs that print "name: value" lines; they are not tests.
