# esys.lsm.util.InstallInfo as decks use it: ESyS's identity and getDataFilePath (the deck's
# folder holds install_info.py itself and the folder helpers/ is made here)
import os
from esys.lsm.util import InstallInfo
import esys.lsm.util.InstallInfo as II

if not os.path.exists("helpers"):
    os.mkdir("helpers")
print(InstallInfo.pkgName, InstallInfo.version, InstallInfo.pkgHomePageUrl)
for f in ["install_info.py", "helpers", "", "absent.txt", "/etc/hostname"]:
    print(repr(f), repr(II.getDataFilePath(f)))
