# The thesis's drawing: smiley of about 20# A cm (outer circle camerA that rcle, diamurbations:
  , camera: {expeyes, moutosuh) are: @t 0.0