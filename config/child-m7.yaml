# The Cortex-M7 child's detector (firmware/m7): Table 1 of the paper with room for 64
# candidate groups instead of 512, so that the detector's RAM at VGA (state, row band and
# stack) stays within 64 KiB. The firmware has these values built in; `mdock features
# --config config/child-m7.yaml` gives the same detections on the host (make embedded
# compares them). A frame with more groups says capacity_exceeded.
detector:
  max_groups: 64
  rotated_check: false        # the streaming detector has the axis-aligned check only
  small_check_offset_px: 0    # and searches at check_offset_px only
  large_check_offset_px: 0
  white_balance: false        # and classifies rows before the frame's white balance is known
  check_blocks: false         # and keeps no pixels of the blocks to look at
  subpixel_ends: false        # nor beyond the border's ends
  second_look: false          # nor the frame, for a second look at it
