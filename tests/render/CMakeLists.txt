# Tests of granclock_render land here.
