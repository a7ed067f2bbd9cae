row = 'x' * 1000
print(len(','.join([row] * 1000000)))
