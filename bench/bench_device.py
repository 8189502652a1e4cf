"""Which device and Mesa a benchmark ran on: every benchmark prints this line first, so that
figures from Debian 12's Mesa 22.3 and from bookworm-backports' Mesa 25 (ORBIT_MESA=backports in
scripts/setup.sh, chosen per process with VK_DRIVER_FILES) are never mixed up."""
import os
import subprocess


def describe(orbit):
    """'device: <`orbit devices`' default row>; VK_DRIVER_FILES=...'."""
    env = dict(os.environ)
    env.setdefault("XDG_RUNTIME_DIR", "/tmp")
    proc = subprocess.run([str(orbit), "devices"], capture_output=True, text=True, env=env)
    where = f"VK_DRIVER_FILES={os.environ.get('VK_DRIVER_FILES', '(unset)')}"
    row = next((line for line in proc.stdout.splitlines() if line.endswith("(default)")), None)
    if proc.returncode != 0 or row is None:
        return f"device: unknown ({proc.stderr.strip() or 'no default device'}); {where}"
    return f"device: {' '.join(row.split()[1:-1])}; {where}"
