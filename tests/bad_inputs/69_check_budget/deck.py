# waits for a condition only time steps would bring
while True:
    pass
