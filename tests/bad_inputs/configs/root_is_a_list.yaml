# expect: line=3 key=<document> text="expected a mapping"
# wrong type: the document is a list, not a mapping
- name: bad_input
- requirements: ../../../requirements/medium_multicopter.yaml
