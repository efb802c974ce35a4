# Tests of granclock_runfile land here.
