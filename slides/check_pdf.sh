#!/usr/bin/env bash
# Checks one built PDF of the slides (a ctest test, after slides_build):
#   slides/check_pdf.sh PDF PAGES IMAGES LOG
# - it has exactly PAGES pages (every overlay step is a page; both languages have the same count);
# - exactly IMAGES distinct raster figures are embedded, none shown coarser than 100 pixels per inch
#   (a figure blown up past its resolution would look blurred on a projector);
# - LaTeX's LOG has no overfull box: no text runs off a slide, nothing overflows a frame.
set -euo pipefail
pdf=$1 expected_pages=$2 expected_images=$3 log=$4
status=0

pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
if [ "$pages" != "$expected_pages" ]; then
  echo "$pdf: $pages pages, expected $expected_pages (slides/CMakeLists.txt: slides_pages)"
  status=1
fi

# pdfimages -list: two header lines, then one line per image drawn on a page; the 3rd column is the
# kind (image, or smask for an alpha channel), the 11th the object number, the 13th the x-ppi.
list=$(pdfimages -list "$pdf" | awk 'NR > 2 && $3 == "image"')
images=$(awk '{print $11}' <<<"$list" | sort -u | grep -c . || true)
if [ "$images" != "$expected_images" ]; then
  echo "$pdf: $images distinct figures embedded, expected $expected_images (slides/CMakeLists.txt: slides_images)"
  status=1
fi
coarse=$(awk '$13 < 100 {print "page " $1 ": a " $4 "x" $5 " figure at " $13 " ppi"}' <<<"$list")
if [ -n "$coarse" ]; then
  echo "$pdf: figures enlarged past their resolution:"
  echo "$coarse"
  status=1
fi

if grep -n -A2 '^Overfull \\[hv]box' "$log"; then
  echo "$log: overfull boxes (above): something does not fit on its slide"
  status=1
fi

if [ "$status" -eq 0 ]; then
  echo "$pdf: $pages pages, $images figures, no overfull box"
fi
exit "$status"
