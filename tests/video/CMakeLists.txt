# Tests of granclock_video land here.
