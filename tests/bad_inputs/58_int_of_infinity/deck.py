print(int(float('inf')))
