// Runtime sources land here.
