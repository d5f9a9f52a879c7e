# The Cortex-M7 child's detector (firmware/m7): Table 1 of the paper with room for 64
# candidate groups instead of 512, so that the detector's RAM at VGA (state, row band and
# stack) stays within 64 KiB. The firmware has these values built in; `mdock features
# --config config/child-m7.yaml` gives the same detections on the host (make embedded
# compares them). A frame with more groups says capacity_exceeded.
detector:
  max_groups: 64
