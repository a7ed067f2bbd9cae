set pagination off
set breakpoint pending on
set confirm off
source tr3/tr3.py
run
python OUT.flush(); OUT.close()
kill
