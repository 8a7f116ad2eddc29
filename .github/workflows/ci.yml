# The same check as CI: .ci/run on a clean checkout (Debian, root, 2 cores).
name: ci
on:
  push:
    branches: [main]
  pull_request:
jobs:
  ci:
    runs-on: ubuntu-latest
    container:
      image: python:3.11-bookworm
      options: --privileged
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - name: .ci/run
        run: bash .ci/run
