robot: xyz
