arena: &a {nest_center: *a}
