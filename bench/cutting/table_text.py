"""A table of cells printed as aligned-by-spaces text or as a Markdown table (for docs/), shared by the
bench/cutting scripts."""


def print_table(head, rows, markdown):
    """head: column titles; rows: lists of cell strings."""
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("| " + " | ".join("---" for _ in head) + " |")
    else:
        print("  ".join(head))
    for cells in rows:
        print(("| " + " | ".join(cells) + " |") if markdown else "  ".join(cells))
