# expect: CP102, CP105, CP122
products:
  - name: box
    parts: [base, lid, hinge]
    connections:
      - {name: c1, parts: [base, lid], kind: plane}
      - {name: c2, parts: [lid, hinge], kind: snap}
      - {name: c3, parts: [hinge, hinge], kind: weld}
      - {name: c4, parts: [base, handle], kind: screw}
    precedence:
      - {before: c1, after: c2}
      - {before: c2, after: c1}
      - {before: c9, after: c1}
