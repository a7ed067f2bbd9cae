# The standard library that decks use: os, os.path, shutil, time, random (CPython's generator to
# the bit). Run by CPython and by esys-rs in fresh folders; both must print the same.
from __future__ import print_function
import os, shutil, time, random
import os.path

print(os.path.join("a", "b", "c.txt"), os.path.join("/abs", "x"), os.path.join("a/", "b"))
print(os.path.splitext("dir.x/file.tar.gz"), os.path.splitext(".bashrc"), os.path.splitext("noext"))
print(os.path.basename("/x/y/z.geo"), os.path.dirname("/x/y/z.geo"), os.path.split("a/b"), os.path.split("b"))
random.seed(42)
print(random.random(), random.randint(1, 10), random.random(), random.uniform(2, 3), random.choice([5, 6, 7]))
l = list(range(10))
random.shuffle(l)
print(l, random.randrange(100), random.randrange(-5, 5))
random.seed(12345678901234)
print([random.randint(0, 10 ** 12) for i in range(3)])
random.seed(-7)
print(repr(random.random()))
t0 = time.time()
print(os.path.exists("stdlib_py3.py"), os.path.exists("nothere"), os.path.isdir("."), os.path.isfile("."), time.time() >= t0)
os.makedirs("out/sub", exist_ok=True)
os.mkdir("out/sub2")
f = open("out/a.txt", "w")
f.write("hi\n")
f.close()
shutil.copy("out/a.txt", "out/sub")
shutil.copyfile("out/a.txt", "out/b.txt")
os.rename("out/b.txt", "out/c.txt")
os.remove("out/sub/a.txt")
print(sorted(os.listdir("out")), os.listdir("out/sub"), open("out/c.txt").read().strip())
