format: jb-book
root: book/index
parts:
  - caption: The data
    chapters:
      - file: book/dataset
  - caption: Reproducing the paper
    chapters:
      - file: book/table1
      - file: book/deep
      - file: book/tree
  - caption: Beyond the paper
    chapters:
      - file: book/honest
      - file: book/robustness
      - file: book/closed_loop
  - caption: Running it yourself
    chapters:
      - file: book/scale
