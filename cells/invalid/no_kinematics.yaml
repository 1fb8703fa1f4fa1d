# expect: CP108
robots:
  - {name: r1, payload: 5 kg}
