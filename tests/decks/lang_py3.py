# Pure-Python deck exercising the language subset esys-rs evaluates. The test runs it with CPython
# and with esys-rs and requires identical output.
import sys
import math
from math import sqrt, pi

a, b = 3, 4
c = d = 2.5
a += 1
b -= 2
c *= 3
d /= 4
print(a, b, c, d)
print(7 // 2, -7 // 2, 7 % 3, -7 % 3, 2 ** 10, 2 ** -1, 7.5 // 2, -7.5 % 2)
print(1 < 2 < 3, 1 < 2 > 3, 3 == 3.0, 2 != 2, not True, True and False, 0 or "x", None is None)
print(10 / 4, 1e-5, 1.5e20, 1e16, 123456789.0, 0.1 + 0.2, -0.0, 1.0, 100.0 / 3.0)
x = 5 if a > 3 else 6
print("cond", x)
for i in range(3):
    if i == 0:
        print("zero")
    elif i == 1:
        print("one")
    else:
        print("other", i)
for i in range(10, 0, -3):
    print(i, end=" ")
print()
n = 0
while True:
    n += 1
    if n % 2 == 0:
        continue
    if n > 7:
        break
print("n", n)
for k in []:
    pass
else:
    print("for-else ran")


def f(x, y=2, *rest, **kw):
    return x * y + len(rest)


print(f(3), f(3, 4), f(1, 2, 3, 4), f(y=5, x=2))


class Base:
    scale = 10

    def __init__(self, v):
        self.v = v

    def value(self):
        return self.v * self.scale


class Child(Base):
    def __init__(self, v, w):
        Base.__init__(self, v)
        self.w = w

    def value(self):
        return Base.value(self) + self.w


obj = Child(2, 5)
print(obj.value(), obj.v, Child.scale)
lst = [1, 2, 3, 4, 5]
lst.append(6)
lst[0] = 10
print(lst, lst[1:3], lst[::-1], lst[-2:], len(lst), sum(lst), min(lst), max(lst))
print(sorted([3, 1, 2]), sorted([[2, "b"], [1, "a"]]), [v * v for v in range(5) if v % 2 == 0])
t = (1, "two", 3.0)
dct = {"a": 1, "b": 2}
dct["c"] = 3
print(t, t[1], dct, dct["b"], len(dct), "a" in dct, 4 in lst)
for key, val in dct.items():
    print(key, val)
print("%d %5.2f %e %g %s %r %03d %-4s|" % (42, 3.14159, 12345.678, 0.0001, "str", "rep", 7, "ab"))
print("{} {} {name}".format(1, "x", name="z"), "{0:.3f}".format(2.0 / 3.0))
print("a,b,c".split(","), " pad ".strip(), "-".join(["x", "y"]), "abc".upper(), "Hello".startswith("He"), "x" * 3)
print(abs(-3), abs(-2.5), round(2.675, 2), round(3.5), int(3.9), int("12"), float("1.5"), str(1.25), bool(0))
print(sqrt(16.0), math.floor(2.7), math.ceil(2.1), round(math.sin(pi / 6), 12), math.atan2(1.0, 1.0), math.exp(1.0), math.log(100.0, 10))
g = lambda z: z * 2
print(g(21), list(map_like) if False else "no map")  if False else print(g(21))
print(len(sys.argv) >= 1, divmod(17, 5), list(zip([1, 2], [3, 4])), list(enumerate(["a", "b"])))
nested = [[1, 2], [3, 4]]
nested[1][0] = 30
print(nested, [r[1] for r in nested])


def fact(k):
    if k <= 1:
        return 1
    return k * fact(k - 1)


print(fact(10), fact(20))
total = 0.0
for i in range(1000):
    total += 1.0 / (i + 1)
print(total, repr(total), "%.15g" % total)
if __name__ == "__main__":
    print("main")
# containers that hold themselves print as CPython prints them
cyc = [1]
cyc.append(cyc)
print(cyc, cyc == cyc)
dcyc = {"k": 1}
dcyc["self"] = dcyc
print(dcyc)
# range is lazy (Python 3): len, index, membership and iteration without a list
big = range(0, 10 ** 12, 3)
print(big, len(big), big[-1], 999999999999 in big, 10 in big, 9.0 in big)
for i in range(10 ** 9):
    if i >= 3:
        break
print(i, list(range(10, 0, -3)), sum(range(101)), range(3)[1], len(range(5, 1)))
# integers: floor division and modulo round toward -inf; shifts of any count
print(-7 // 2, -7 % 2, 7 // -2, 7 % -2, -7 // -2, -7 % -2, divmod(-9, 4))
print(2 ** 62, -(2 ** 62) * 2, -5 >> 100, 5 >> 70, 1 << 62, 3 ** 39, (-2) ** 63)
print(-9223372036854775807 - 1, (-9223372036854775807 - 1) % -1, abs(-9223372036854775807))
print("%x %x %d %5d|%-5d|%05d" % (255, -255, -7.9, 42, 42, -42), int(-7.9), int(2 ** 62 + 1))
print(round(2.5, 65536), round(1e300, -400), round(-1e300, -400), round(123.456, -1), round(0.5), round(1.5))
# map, filter, any, all
print(list(map(float, "1 2.5 3".split())), list(map(lambda a, b: a * b, [1, 2, 3], (4, 5))))
print(list(filter(lambda v: v % 2, range(7))), list(filter(None, [0, 1, "", "a", [], [0]])))
print(any([]), all([]), any([0, 0.0, 1]), all([1, "x", 0]), any(v > 2 for v in [1, 3]))
# globals(): a deck names its Runnables at run time (globals()[varname] = Loading(...))
for k in range(2):
    globals()["made_%d" % k] = k * 10


def read_global(name):
    return globals()[name], "made_1" in globals(), globals().get("absent", "none")


print(made_0, made_1, read_global("made_1"), "nothere" in globals())
# with: files are closed (and written) when the block ends; new-style classes
with open("with_test.txt", "w") as fh, open("with_test2.txt", "w") as fh2:
    fh.write("a line\n")
    fh2.write("%d %s\n" % (3, "x"))
with open("with_test.txt") as fh:
    print(fh.read().strip(), open("with_test2.txt").read().split())


class Holder(object):
    def __init__(self, v):
        self.v = v


print(Holder(5).v, isinstance(Holder(1), Holder))
