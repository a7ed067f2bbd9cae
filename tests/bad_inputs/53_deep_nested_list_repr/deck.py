a = []
for i in range(2000):
    a = [a]
print(a)
