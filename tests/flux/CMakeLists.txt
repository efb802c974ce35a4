# Tests of granclock_flux land here.
