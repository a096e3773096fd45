name: [
  {: }
&a [*a, *a]
