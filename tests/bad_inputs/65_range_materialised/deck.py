for i in range(10 ** 9):
    if i > 3:
        break
r = list(range(10 ** 9))
