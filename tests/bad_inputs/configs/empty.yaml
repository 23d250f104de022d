# expect: line=1 key=<document> text="empty document"
# nothing but comments: an empty document (reported at line 1)
# (no keys)
