# expect: 02_syntax_tab_indent.yaml:4:1: error: YAML syntax: a tab indents this line; YAML indents with spaces only
name: x
props:
	- {name: table, asset: ../files/box.glb}
