<?xml version="1.0" encoding="utf-8"?>
<!-- A heterogeneous medium: the density of volumes/smoke.vol (make_volumes.py), scaled,
     fills a null cube that its grid's to_world places over the floor; the albedo is a
     constvolume. A rectangle lamp and a constant environment light it. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="filter_type" value="trilinear"/>

    <integrator type="volpath"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.6, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.4, 0.45, 0.5"/>
    </emitter>
    <medium type="heterogeneous" id="smoke">
        <volume type="gridvolume" name="sigma_t">
            <string name="filename" value="volumes/smoke.vol"/>
            <string name="filter_type" value="$filter_type"/>
            <transform name="to_world"><scale value="1.6"/><translate value="-0.8, 0.05, -0.8"/></transform>
        </volume>
        <volume type="constvolume" name="albedo">
            <rgb name="value" value="0.9, 0.8, 0.7"/>
        </volume>
        <float name="scale" value="6"/>
        <phase type="hg"><float name="g" value="-0.3"/></phase>
    </medium>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="cube" id="bounds">
        <transform name="to_world"><scale value="0.8"/><translate value="0, 0.85, 0"/></transform>
        <bsdf type="null"/>
        <ref name="interior" id="smoke"/>
    </shape>
    <shape type="rectangle" id="lamp">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate value="0.8, 2.6, 0.8"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
</scene>
