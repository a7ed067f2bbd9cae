set pagination off
set breakpoint pending on
set confirm off
source tr_table.py
run
python OUT.close()
