# Tests of the engine and scenes land here.
