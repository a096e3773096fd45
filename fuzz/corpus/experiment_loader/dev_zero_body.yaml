name: dev_zero_body
body: {file: /dev/zero, base: RUA}
