<?xml version="1.0" encoding="utf-8"?>
<!-- High-contrast edges (a visible lamp, a sphere, a panel) for the reconstruction filter given as a parameter: box, tent, gaussian, mitchell, catmullrom or lanczos. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="max_depth" value="-1"/>
    <default name="filter" value="box"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.8, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="$filter"/>
        </film>
    </sensor>
    <shape type="rectangle" id="floor">
        <transform name="to_world">
            <scale value="4"/><rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world">
            <scale value="0.4"/><translate value="0.6, 1.3, -0.8"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.9, 0.9"/></bsdf>
    </shape>
</scene>
