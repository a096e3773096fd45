name: directory_body
body: {file: ../bodies, base: RUA}
