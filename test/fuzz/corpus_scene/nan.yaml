table: {size_x: .nan}
