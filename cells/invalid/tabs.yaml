# expect: CP006
robots:
	- name: r1
