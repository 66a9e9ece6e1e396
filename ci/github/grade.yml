# Grades the two files of this repository on every push and reports the points to GitHub
# Classroom (the kit puts this file at .github/workflows/grade.yml; ci/README.md explains it).
# The names are those GitHub Classroom gives its own autograding workflow and job, which its
# points are said to be looked up by. In Classroom, add no autograding tests of its own: its
# generated workflow would replace this one.
name: Autograding Tests
on: [push, repository_dispatch, workflow_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    # The course's system, where scripts/install-deps.sh names the packages.
    container: debian:bookworm
    timeout-minutes: 30
    steps:
      - name: Checkout code
        uses: actions/checkout@v4
      - name: Install the packages
        run: bash scripts/install-deps.sh --student
      - name: Build the grader
        run: cmake --preset default && cmake --build --preset default --target grade
      # The report into the job's summary page; the points into the step's outputs; for the
      # reporter, its runners (a check each, two for a check with part of its points) into the
      # output `runners` and their results into the job's environment (<RUNNER>_RESULTS).
      # --lang ru for the reports in Russian.
      - name: Grade
        id: grade
        run: bash scripts/ci-grade.sh --platform github --lang en
      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: grade-report
          path: grade-report/
          if-no-files-found: warn
          retention-days: 30
      - name: Autograding Reporter
        if: always()
        uses: classroom-resources/autograding-grading-reporter@v1
        with:
          runners: "${{ steps.grade.outputs.runners }}"
