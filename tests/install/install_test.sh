#!/bin/sh
# install_test.sh MODE BUILD SOURCE WORK VERSION — tests/install (install.*):
#   prefix        cmake --install BUILD into WORK/prefix (the fixture of the others)
#   find_package  tests/install/consumer configured against WORK/prefix, built, run (three libraries)
#   pkg_config    consumer.c compiled with `cc $(pkg-config --cflags --libs voroplan)`, run
#   m4f           tests/install/consumer cross-compiled for the Cortex-M4F (vp_add_library from the
#                 installed sources), the ELF checked: ARM, hard-float, the planner linked in
#   m4f_install   voroplan itself configured for the M4F and installed (a firmware install): the
#                 consumer imports its libvoroplan.a (voroplan::voroplan), and builds vp_add_library too
#   subdir        tests/install/subdir (add_subdirectory of SOURCE): only the library is built
#   fetchcontent  the same project taking voroplan with FetchContent from an archive of SOURCE
#   deb           cpack -G DEB: voroplan_VERSION_ARCH.deb, its listing checked, installed by dpkg into
#                 a clean root (its own empty database, dpkg --root), dpkg -L checked against what a
#                 user expects, the Depends against the programs' libraries, vp_plan and the Python
#                 classes run from there, then removed (dpkg -r) without a trace
# Every step prints what it runs; the first failure exits 1.
set -eu
mode=$1 build=$2 src=$3 work=$4 version=$5
fail() { echo "FAIL: $*"; exit 1; }
run() { echo "+ $*"; "$@" || fail "$* (exit $?)"; }
prefix=$work/prefix

case "$mode" in
prefix)
    rm -rf "$prefix"
    run cmake --install "$build" --prefix "$prefix"
    ;;
find_package)
    b=$work/find_package
    rm -rf "$b"
    run cmake -S "$src/tests/install/consumer" -B "$b" -DCMAKE_PREFIX_PATH="$prefix" \
        -DVP_EXPECT_VERSION="$version" -DCMAKE_BUILD_TYPE=
    run cmake --build "$b"
    for v in default host small; do
        out=$("$b/consumer_$v") || fail "consumer_$v: $out"
        echo "$out"
        case "$v" in
        default) echo "$out" | grep -q "VP_MAX_OBSTACLES 64, sizeof(vp_real) 8" || fail "consumer_default: not the default configuration" ;;
        host) echo "$out" | grep -q "VP_MAX_OBSTACLES 12000, sizeof(vp_real) 8" || fail "consumer_host: not the host configuration" ;;
        small) echo "$out" | grep -q "VP_MAX_OBSTACLES 8, sizeof(vp_real) 4" || fail "consumer_small: not its own configuration" ;;
        esac
    done
    ;;
pkg_config)
    b=$work/pkg_config
    rm -rf "$b"; mkdir -p "$b"
    export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
    pcv=$(pkg-config --modversion voroplan) || fail "pkg-config finds no voroplan in $PKG_CONFIG_PATH"
    [ "$pcv" = "$version" ] || fail "voroplan.pc says $pcv, the build $version"
    # shellcheck disable=SC2046
    run cc -std=c99 -Wall -Wextra -Werror -DVP_EXPECT_VERSION="$version" -o "$b/consumer" \
        "$src/tests/install/consumer/consumer.c" $(pkg-config --cflags --libs voroplan)
    out=$("$b/consumer") || fail "consumer: $out"
    echo "$out"
    echo "$out" | grep -q "consumer: OK" || fail "no OK"
    ;;
m4f|m4f_install)
    b=$work/$mode
    rm -rf "$b"
    command -v arm-none-eabi-gcc >/dev/null || fail "arm-none-eabi-gcc not installed (tools/setup --firmware)"
    tc=$src/tools/toolchains/arm-none-eabi-m4f.cmake
    if [ "$mode" = m4f ]; then
        # the host install: vp_add_library builds the installed sources for the target
        dir=$prefix elfs=consumer_fw imported=OFF
    else
        # a firmware install (voroplan configured with the M4F toolchain, cmake --install): its
        # libvoroplan.a (float, no asserts, the M4F's flags) is imported as voroplan::voroplan
        dir=$b/prefix elfs="consumer_fw consumer_fw_imported" imported=ON
        run cmake -S "$src" -B "$b/voroplan" -DCMAKE_TOOLCHAIN_FILE="$tc" -DVP_FW_EXAMPLE=OFF -DCMAKE_BUILD_TYPE=MinSizeRel
        run cmake --build "$b/voroplan"
        run cmake --install "$b/voroplan" --prefix "$dir"
        [ -f "$dir/lib/libvoroplan.a" ] && [ ! -e "$dir/lib/libvoroplan_host.a" ] || fail "firmware install: libraries"
        [ ! -d "$dir/bin" ] || fail "firmware install: programs installed"
        arm-none-eabi-readelf -h "$dir/lib/libvoroplan.a" | grep -q "Machine:.*ARM" || fail "installed libvoroplan.a is not ARM code"
        pcf=$(PKG_CONFIG_PATH="$dir/lib/pkgconfig" pkg-config --cflags voroplan) || fail "pkg-config (firmware install)"
        case "$pcf" in *-DVP_REAL_FLOAT*-DVP_NO_ASSERT*) ;; *) fail "firmware voroplan.pc Cflags: $pcf" ;; esac
        echo "firmware voroplan.pc: $pcf"
    fi
    run cmake -S "$src/tests/install/consumer" -B "$b/consumer" -DCMAKE_TOOLCHAIN_FILE="$tc" \
        -Dvoroplan_DIR="$dir/lib/cmake/voroplan" -DVP_EXPECT_VERSION="$version" -DVP_EXPECT_IMPORTED=$imported \
        -DCMAKE_BUILD_TYPE=MinSizeRel
    run cmake --build "$b/consumer"
    for e in $elfs; do
        elf=$b/consumer/$e.elf
        arm-none-eabi-readelf -h "$elf" | grep -q "Machine:.*ARM" || fail "$elf is not an ARM ELF"
        arm-none-eabi-readelf -A "$elf" | grep -q "Tag_ABI_VFP_args: VFP registers" || fail "$elf is not hard-float"
        for s in vp_planner_init vp_planner_build vp_planner_plan; do
            arm-none-eabi-nm "$elf" | grep -q " T $s\$" || fail "$s not linked into $elf"
        done
        arm-none-eabi-size "$elf"
        if grep -E '^ \.text\.(malloc|free|_malloc_r|_free_r|_sbrk|_sbrk_r)([[:space:]]|$)' "$b/consumer/$e.map"; then
            fail "heap in $e"
        fi
    done
    if [ "$mode" = m4f_install ]; then
        grep -q "$dir/lib/libvoroplan.a(vp_planner.c" "$b/consumer/consumer_fw_imported.map" ||
            fail "consumer_fw_imported does not take vp_planner from the installed libvoroplan.a"
        echo "m4f_install: the firmware install's voroplan::voroplan links for the Cortex-M4F"
    else
        echo "m4f consumer: consumer_fw links the installed sources for the Cortex-M4F"
    fi
    ;;
subdir|fetchcontent)
    b=$work/$mode
    rm -rf "$b"; mkdir -p "$b"
    if [ "$mode" = subdir ]; then
        how="-DVOROPLAN_SOURCE_DIR=$src"
    else
        # the source tree as a release archive would hold it (no build trees, no .git)
        run tar -czf "$b/voroplan-src.tar.gz" -C "$src" --exclude=./build --exclude=./.git --exclude='./build-*' \
            --transform 's|^\.|voroplan-'"$version"'|' .
        how="-DVOROPLAN_URL=file://$b/voroplan-src.tar.gz"
        b=$b/build
    fi
    run cmake -S "$src/tests/install/subdir" -B "$b" "$how" \
        -DVP_EXPECT_VERSION="$version" -DCMAKE_BUILD_TYPE=
    run cmake --build "$b"
    out=$("$b/consumer") || fail "consumer: $out"
    echo "$out"
    echo "$out" | grep -q "VP_MAX_OBSTACLES 64, sizeof(vp_real) 8" || fail "consumer: not the default configuration"
    out=$("$b/consumer_small") || fail "consumer_small: $out"
    echo "$out"
    echo "$out" | grep -q "VP_MAX_OBSTACLES 8, sizeof(vp_real) 4" || fail "consumer_small: not its own configuration"
    extra=$(find "$b" -path "$b/_deps/voroplan-src" -prune -o -type f -perm -u+x \
        \( -name 'vp_*' -o -name 'test_*' -o -name 'check_*' \) -print | head -n 5)
    [ -z "$extra" ] || fail "add_subdirectory built voroplan's programs or tests: $extra"
    for d in "$b/voroplan" "$b/_deps/voroplan-build"; do
        [ ! -d "$d/apps" ] && [ ! -d "$d/tests" ] || fail "apps/ or tests/ configured in $d"
    done
    [ "$mode" = subdir ] || [ -f "$b/_deps/voroplan-src/lib/voroplan.cmake" ] || fail "no FetchContent source tree"
    n=$(cd "$b" && ctest -N | sed -n 's/^Total Tests: //p')
    [ "$n" = 0 ] || fail "$n voroplan tests registered in the consumer"
    echo "$mode: only the library was built"
    ;;
deb)
    b=$work/deb
    rm -rf "$b"; mkdir -p "$b/root"
    command -v dpkg-deb >/dev/null || fail "dpkg-deb not installed"
    run cpack -G DEB --config "$build/CPackConfig.cmake" -B "$b"
    arch=$(dpkg --print-architecture)
    deb=$b/voroplan_${version}_${arch}.deb
    [ -f "$deb" ] || fail "no $deb (cpack wrote: $(ls "$b"))"
    [ "$(dpkg-deb -f "$deb" Package)" = voroplan ] || fail "Package field"
    [ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "Version field: $(dpkg-deb -f "$deb" Version)"
    [ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || fail "Architecture field"
    dpkg-deb -f "$deb" Depends
    dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$b/list"
    echo "$(wc -l < "$b/list") entries in $deb"
    expect="/usr/bin/vp_plan /usr/bin/vp_bench
/usr/include/voroplan/voroplan.h /usr/include/voroplan/vp_config.h /usr/include/voroplan/vp_version.h
/usr/include/voroplan/vp_host_config.h
/usr/lib/libvoroplan.a /usr/lib/libvoroplan_host.a /usr/lib/pkgconfig/voroplan.pc
/usr/lib/cmake/voroplan/voroplanConfig.cmake /usr/lib/cmake/voroplan/voroplanConfigVersion.cmake
/usr/lib/cmake/voroplan/voroplanTargets.cmake
/usr/share/voroplan/voroplan.cmake /usr/share/voroplan/src/vp_planner.c /usr/share/voroplan/examples/vp_client.py
/usr/share/doc/voroplan/README.md"
    for f in "$src"/lcmtypes/*.lcm; do expect="$expect /usr/share/voroplan/lcmtypes/$(basename "$f")"; done
    if [ -n "${VP_EXPECT_LCM:-}" ]; then
        expect="$expect /usr/bin/vp_daemon /usr/bin/vp_fake_sensor /usr/lib/python3/dist-packages/voroplan/__init__.py"
        for f in "$src"/lcmtypes/*.lcm; do
            expect="$expect /usr/lib/python3/dist-packages/voroplan/$(basename "$f" .lcm).py"
        done
        [ -z "${VP_EXPECT_JAR:-}" ] || expect="$expect /usr/share/java/voroplan_lcmtypes.jar"
        [ ! -f "$src/apps/vp_daemon/vp_daemon.service" ] || expect="$expect /usr/lib/systemd/system/vp_daemon.service"
    fi
    [ ! -d "$src/docs" ] || for f in "$src"/docs/*.md; do expect="$expect /usr/share/doc/voroplan/docs/$(basename "$f")"; done
    missing=0
    for f in $expect; do
        grep -qx "$f" "$b/list" || { echo "missing from the package: $f"; missing=1; }
    done
    # nothing outside /usr, nothing from the build tree
    if grep -v '^/usr' "$b/list" | grep -v '^/$'; then fail "files outside /usr"; fi
    if grep -E 'CMakeFiles|\.o$|/build/' "$b/list"; then fail "build-tree files in the package"; fi
    [ "$missing" = 0 ] || fail "the package lacks what a user expects"
    # installed by dpkg into a clean root: an empty package database of its own (dpkg --root: the
    # files under ROOT, the database in ROOT/var/lib/dpkg). The root holds no libc6 & co., so their
    # absence is forced (--force-depends); that the Depends name the right packages is checked below.
    root=$b/root
    mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" "$root/var/lib/dpkg/triggers" || fail "mkdir"
    : > "$root/var/lib/dpkg/status"; : > "$root/var/lib/dpkg/available"
    run dpkg --root="$root" --force-depends --install "$deb"
    st=$(dpkg --root="$root" -s voroplan | sed -n 's/^Status: //p')
    [ "$st" = "install ok installed" ] || fail "dpkg -s voroplan in the clean root: Status '$st'"
    echo "dpkg -s voroplan: $st"
    dpkg --root="$root" -L voroplan > "$b/installed" || fail "dpkg -L voroplan"
    echo "dpkg -L voroplan: $(wc -l < "$b/installed") paths"
    for f in $expect; do
        grep -qx "$f" "$b/installed" || fail "dpkg -L does not list $f"
        [ -f "$root$f" ] || fail "dpkg -L lists $f, not in the root"
    done
    # dpkg -L is the package's listing, and nothing else is in the root's /usr
    sort -u "$b/list" | grep -v '^/$' | sed 's|/$||' > "$b/list.sorted"
    sort -u "$b/installed" | grep -v '^/\.$' > "$b/installed.sorted"
    cmp -s "$b/list.sorted" "$b/installed.sorted" || { diff "$b/list.sorted" "$b/installed.sorted"; fail "dpkg -L differs from the package's listing"; }
    (cd "$root" && find usr | sed 's|^|/|' | sort) > "$b/root.files"
    grep -vxF -f "$b/installed.sorted" "$b/root.files" && fail "files in the root that dpkg -L does not list"
    # Depends: every shared library the packaged programs need (NEEDED) is in a package it names
    deps=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed 's/[[:space:]]//g; s/(.*//')
    for prog in "$root"/usr/bin/*; do
        [ "$(head -c 4 "$prog" | od -An -c | tr -d ' ')" = "177ELF" ] || continue
        for lib in $(readelf -d "$prog" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p'); do
            path=$(ldconfig -p | awk -v l="$lib" '$1 == l && /x86-64|64bit|AArch64/ {print $NF; exit}')
            [ -n "$path" ] || path=$(ldconfig -p | awk -v l="$lib" '$1 == l {print $NF; exit}')
            [ -n "$path" ] || fail "$(basename "$prog") needs $lib, not found by ldconfig"
            pkg=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | head -n 1 | sed 's/[:,].*//')
            [ -n "$pkg" ] || pkg=$(dpkg -S "$path" 2>/dev/null | head -n 1 | sed 's/[:,].*//')
            [ -n "$pkg" ] || fail "$(basename "$prog") needs $lib ($path), which no Debian package of this host holds"
            echo "$deps" | grep -qx "$pkg" || fail "$(basename "$prog") needs $lib from $pkg, not in Depends: $deps"
        done
    done
    echo "Depends covers every library the programs need: $(echo $deps)"
    # regression (docs/README.md once overwrote the top-level README.md in the doc directory)
    cmp -s "$root/usr/share/doc/voroplan/README.md" "$src/README.md" || fail "the packaged README.md is not the top-level one"
    for f in "$src"/docs/*.md; do
        cmp -s "$root/usr/share/doc/voroplan/docs/$(basename "$f")" "$f" || fail "packaged docs/$(basename "$f") differs"
    done
    out=$("$root/usr/bin/vp_plan" --version) || fail "vp_plan --version from the package"
    [ "$out" = "vp_plan (voroplan) $version" ] || fail "packaged vp_plan --version: $out"
    echo "$out"
    out=$("$root/usr/bin/vp_plan" plan "$src/tests/data/default.json") || fail "packaged vp_plan plan default.json"
    echo "$out" | grep -q '"status":"ok"' || fail "packaged vp_plan: $out"
    if [ -n "${VP_EXPECT_LCM:-}" ]; then
        run env PYTHONPATH="$root/usr/lib/python3/dist-packages" python3 -c \
            'import voroplan; m = voroplan.plan_request_t(); m.request_id = 7; d = voroplan.plan_request_t.decode(m.encode()); assert d.request_id == 7; print("python: voroplan.plan_request_t round trip ok")'
        run env PYTHONPATH="$root/usr/lib/python3/dist-packages" python3 "$root/usr/share/voroplan/examples/vp_client.py" --help
    fi
    # and removed: nothing of it is left
    run dpkg --root="$root" --remove voroplan
    left=$(cd "$root" && { [ ! -d usr ] || find usr -type f; } | head -n 5)
    [ -z "$left" ] || fail "dpkg -r left files behind: $left"
    echo "deb: $deb ok"
    ;;
*) echo "install_test.sh: unknown mode $mode" >&2; exit 2 ;;
esac
