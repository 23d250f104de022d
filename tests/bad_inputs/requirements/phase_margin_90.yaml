# expect: line=8 key=requirements[0].phase_margin_deg text="below 90"
# out of range: a 90 degree phase margin
requirements:
  - id: "4"
    type: margins
    at: u
    gain_margin_db: 12
    phase_margin_deg: 90
