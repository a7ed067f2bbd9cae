print('{:.65536f}'.format(1.0))
