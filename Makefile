# Convenience targets; the build itself is CMake (build/). See README.md.
#   make            build lcmsph (Release)
#   make test       the README test command (bash scripts/test.sh)
#   make reproduce  run the paper's section 6 studies (cached in runs/reproduction) and write
#                   docs/reproduction/REPORT.md with its figures; resumes where it stopped
BUILD ?= build
JOBS ?= 2

.PHONY: all test reproduce
all:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS) --target lcmsph

test:
	bash scripts/test.sh

reproduce: all
	/usr/bin/python3 tools/reproduce.py --binary $(BUILD)/lcmsph --jobs $(JOBS)
