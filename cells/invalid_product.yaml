# A product that cannot be assembled: the pin is held from both sides. The
# cap only leaves the pin upwards (+z) and the base only downwards (-z), and
# the pin passes through both: `cellplan assembly` exits 1 and names the
# subassembly and the connections that block every direction.
products:
  - name: locked_pin
    parts: [cap, pin, base]
    connections:
      - {name: c1, parts: [cap, pin], kind: press_fit, free: ["+z"]}
      - {name: c2, parts: [base, pin], kind: press_fit, free: ["-z"]}
      - {name: c3, parts: [cap, base], kind: screw, free: ["+x"]}
