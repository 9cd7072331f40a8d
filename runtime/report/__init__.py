"""The report layer: figures (`plots`), the reproduction report (`reproduce`) and the command
line (`cli`). The top of the stack: nothing below imports it.
"""
