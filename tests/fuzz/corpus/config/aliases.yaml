a: &a [1, 1]
b: &b [*a, *a]
render: {frames_at_s: *a}
