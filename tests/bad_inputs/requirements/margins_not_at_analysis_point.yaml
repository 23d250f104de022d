# expect: line=6 key=requirements[0].at text="unknown signal 'y'"
# margins at a signal that is no analysis point
requirements:
  - id: "4"
    type: margins
    at: y
    gain_margin_db: 12
    phase_margin_deg: 45
